"""The Python API of hairline and its command line: known answers, conversions, validation."""

import os
import subprocess
import sys

import numpy as np
import pytest

import hairline

INF = np.inf


def straight(r=0.1):
    """The straight segment from (-1,0,0) to (1,0,0), Bezier points at thirds, constant radius."""
    xs = (-1.0, -1.0 / 3.0, 1.0 / 3.0, 1.0)
    return np.array([[x, 0.0, 0.0, r] for x in xs])


def ray(o, d, tmin=0.0, tmax=INF):
    return np.array([o[0], o[1], o[2], tmin, d[0], d[1], d[2], tmax], dtype=np.float64)


HIT_RAY = ray((0.2, 0, 5), (0, 0, -1))
MISS_RAY = ray((5, 5, 5), (0, 0, -1))


def pairs():
    """Two pairs: a perpendicular hit at t = 4.9 (u = 0.6) and a far miss."""
    return np.stack([straight(), straight()]), np.stack([HIT_RAY, MISS_RAY])


SOLID_CAPS = [("round", "closed"), ("disc", "closed"), ("disc", "open")]


# --------------------------------------------------------------------------- #
# known answers
# --------------------------------------------------------------------------- #


@pytest.mark.parametrize("solid,caps", SOLID_CAPS)
def test_first_hit_known_answer(solid, caps):
    c, r = pairs()
    h = hairline.intersect_pairs(c, r, solid=solid, caps=caps)
    assert isinstance(h, hairline.FirstHits)
    assert len(h) == 2
    assert h.t[0] == pytest.approx(4.9, abs=1e-9)
    assert h.u[0] == pytest.approx(0.6, abs=1e-6)
    assert h.entering[0]
    assert h.normal[0] == pytest.approx([0, 0, 1], abs=1e-6)  # u is good to ~1e-7
    assert abs(h.v[0]) < 1e-6  # faces the ray
    assert h.t[1] == INF and not h.entering[1]
    assert np.isnan(h.u[1]) and np.isnan(h.normal[1]).all()
    assert h.hit.tolist() == [True, False]
    assert h.t.dtype == np.float64 and h.entering.dtype == bool and h.normal.shape == (2, 3)


@pytest.mark.parametrize("solid,caps", SOLID_CAPS)
def test_all_crossings_known_answer(solid, caps):
    c, r = pairs()
    a = hairline.intersect_pairs(c, r, solid=solid, caps=caps, query="all")
    assert isinstance(a, hairline.AllCrossings)
    assert len(a) == 2
    assert a.offsets.tolist() == [0, 2, 2]
    assert a.offsets.dtype == np.int64
    assert a.counts.tolist() == [2, 0]
    first = a.crossings_of(0)
    assert len(first) == 2
    assert first.t == pytest.approx([4.9, 5.1], abs=1e-9)
    assert first.entering.tolist() == [True, False]
    assert first.normal[1] == pytest.approx([0, 0, -1], abs=1e-6)
    assert len(a.crossings_of(1)) == 0
    assert len(a.crossings_of(-1)) == 0
    with pytest.raises(IndexError):
        a.crossings_of(2)


@pytest.mark.parametrize("solid,caps", SOLID_CAPS)
def test_any_hit_known_answer(solid, caps):
    c, r = pairs()
    a = hairline.intersect_pairs(c, r, solid=solid, caps=caps, query="any")
    assert a.dtype == bool and a.tolist() == [True, False]


def test_ray_starting_inside_reports_the_exit():
    c = straight()[None]
    r = ray((0.2, 0, 0), (0, 0, -1))[None]
    for solid in ("round", "disc"):
        h = hairline.intersect_pairs(c, r, solid=solid)
        assert h.t[0] == pytest.approx(0.1, abs=1e-9)
        assert not h.entering[0]


def test_t_is_in_units_of_d():
    c = straight()[None]
    r = ray((0.2, 0, 5), (0, 0, -2))[None]
    assert hairline.intersect_pairs(c, r).t[0] == pytest.approx(2.45, abs=1e-9)


def test_tmax_before_the_hit_misses():
    c = straight()[None]
    r = ray((0.2, 0, 5), (0, 0, -1), 0.0, 4.0)[None]
    assert hairline.intersect_pairs(c, r).t[0] == INF
    assert not hairline.intersect_pairs(c, r, query="any")[0]


def test_empty_batch():
    h = hairline.intersect_pairs(np.zeros((0, 4, 4)), np.zeros((0, 8)))
    assert len(h) == 0 and h.normal.shape == (0, 3)
    a = hairline.intersect_pairs(np.zeros((0, 4, 4)), np.zeros((0, 8)), query="all")
    assert a.offsets.tolist() == [0] and len(a) == 0


def test_float32_and_lists_accepted():
    c, r = pairs()
    h32 = hairline.intersect_pairs(c.astype(np.float32), r.astype(np.float32))
    assert h32.t[0] == pytest.approx(4.9, abs=1e-6)
    hl = hairline.intersect_pairs(c.tolist(), r.tolist())
    assert hl.t[0] == pytest.approx(4.9, abs=1e-9)
    # Non-contiguous views are copied, not misread.
    big = np.zeros((2, 4, 8))
    big[:, :, ::2] = c
    hv = hairline.intersect_pairs(big[:, :, ::2], r)
    assert hv.t[0] == pytest.approx(4.9, abs=1e-9)


def test_sampling_pairs_finds_an_oblique_hit():
    c = straight()[None]
    r = ray((-1.3, 0, 5), (0.3, 0, -1))[None]  # crosses the tube's top (z = 0.1) at t = 4.9, x = 0.17
    h = hairline.sampling_pairs(c, r)
    assert isinstance(h, hairline.FirstHits)
    assert h.t[0] == pytest.approx(4.9, abs=1e-6)
    assert h.entering[0]
    assert hairline.sampling_pairs(c, r, n=64, n1=4, levels=2, eps=1e-3).t[0] == pytest.approx(4.9, abs=1e-4)
    assert hairline.sampling_pairs(c, r, query="any").tolist() == [True]
    assert hairline.sampling_pairs(c, MISS_RAY[None]).t[0] == INF


@pytest.mark.parametrize("solid", ["round", "disc"])
def test_sampling_misses_a_crossing_between_samples_that_the_exact_solvers_find(solid):
    # The ray is inside the hair only while x is in [0.219, 0.221], between the sample planes
    # x = 0.1875 and x = 0.25 of n = 32: the slides' method sees no sign change.
    c = straight()[None]
    r = ray((0.17, 0, 5), (0.01, 0, -1))[None]
    assert hairline.sampling_pairs(c, r).t[0] == INF
    exact = hairline.intersect_pairs(c, r, solid=solid)
    assert exact.t[0] == pytest.approx(4.9, abs=1e-9)


@pytest.mark.parametrize("kw,name", [
    (dict(n=0), "n"), (dict(n1=1), "n1"), (dict(levels=-1), "levels"), (dict(levels=13), "levels"),
    (dict(eps=-1.0), "eps"), (dict(eps=float("nan")), "eps"), (dict(eps=float("inf")), "eps"),
    (dict(n=1.5), "n"),
])
def test_sampling_params_validated(kw, name):
    c, r = pairs()
    with pytest.raises(ValueError, match=rf"\b{name}\b"):
        hairline.sampling_pairs(c, r, **kw)


def test_time_pairs_returns_positive_ns():
    c, r = pairs()
    for solid in ("round", "disc", "sampling"):
        for query in ("first", "any", "all"):
            ns = hairline.time_pairs(c, r, solid=solid, query=query, repeats=2)
            assert ns > 0 and np.isfinite(ns)
    with pytest.raises(ValueError, match="repeats"):
        hairline.time_pairs(c, r, repeats=0)


# --------------------------------------------------------------------------- #
# validation
# --------------------------------------------------------------------------- #


def batch(n=5):
    return np.stack([straight()] * n), np.stack([HIT_RAY] * n)


def bad_curve(kind):
    s = straight()
    if kind == "nan_point":
        s[2, 1] = np.nan
    elif kind == "inf_point":
        s[0, 0] = -np.inf
    elif kind == "inf_radius":
        s[1, 3] = np.inf
    elif kind == "nan_radius":
        s[3, 3] = np.nan
    elif kind == "negative_middle":
        s[:, 3] = (0.1, -0.5, -0.5, 0.1)  # positive ends, r(1/2) < 0
    elif kind == "huge_point":
        s[1, 2] = -2e30  # beyond 2^100, where the solvers' products would overflow
    elif kind == "huge_radius":
        s[2, 3] = 1e31
    return s


@pytest.mark.parametrize("kind,words", [
    ("nan_point", "control point"), ("inf_point", "control point"), ("inf_radius", "radius"),
    ("nan_radius", "radius"), ("negative_middle", "negative"), ("huge_point", "control point coordinate exceeds 2^100"),
    ("huge_radius", "radius exceeds 2^100"),
])
@pytest.mark.parametrize("call", ["first", "any", "all", "sampling", "check"])
def test_bad_curve_rows_name_the_row(kind, words, call):
    c, r = batch()
    c[3] = bad_curve(kind)
    with pytest.raises(ValueError) as e:
        if call == "sampling":
            hairline.sampling_pairs(c, r)
        elif call == "check":
            hairline.check_segments(c)
        else:
            hairline.intersect_pairs(c, r, query=call)
    assert "curves[3]" in str(e.value)
    assert words in str(e.value)


def test_negative_control_radius_with_nonnegative_r_is_valid():
    # Conversions can make a control radius negative while r(u) >= 0: that is allowed.
    s = straight()
    s[:, 3] = (0.1, -0.01, -0.01, 0.1)
    hairline.check_segments(s[None])


def bad_ray(kind):
    r = HIT_RAY.copy()
    if kind == "zero_direction":
        r[4:7] = 0
    elif kind == "nan_direction":
        r[5] = np.nan
    elif kind == "inf_direction":
        r[6] = np.inf
    elif kind == "nan_origin":
        r[0] = np.nan
    elif kind == "inf_origin":
        r[2] = np.inf
    elif kind == "tmin_gt_tmax":
        r[3], r[7] = 2.0, 1.0
    elif kind == "nan_tmin":
        r[3] = np.nan
    elif kind == "nan_tmax":
        r[7] = np.nan
    elif kind == "inf_tmin":
        r[3] = -np.inf
    elif kind == "huge_origin":
        r[1] = 5e30
    return r


@pytest.mark.parametrize("kind,words", [
    ("zero_direction", "direction"), ("nan_direction", "direction"), ("inf_direction", "direction"),
    ("nan_origin", "origin"), ("inf_origin", "origin"), ("tmin_gt_tmax", "tmin"), ("nan_tmin", "tmin"),
    ("nan_tmax", "tmax"), ("inf_tmin", "tmin"), ("huge_origin", "origin coordinate exceeds 2^100"),
])
@pytest.mark.parametrize("call", ["first", "any", "all", "sampling", "check"])
def test_bad_ray_rows_name_the_row(kind, words, call):
    c, r = batch()
    r[2] = bad_ray(kind)
    with pytest.raises(ValueError) as e:
        if call == "sampling":
            hairline.sampling_pairs(c, r)
        elif call == "check":
            hairline.check_rays(r)
        else:
            hairline.intersect_pairs(c, r, query=call)
    assert "rays[2]" in str(e.value)
    assert words in str(e.value)


def test_first_bad_row_is_named():
    c, r = batch(6)
    c[4] = bad_curve("nan_point")
    c[1] = bad_curve("negative_middle")
    with pytest.raises(ValueError, match=r"curves\[1\]"):
        hairline.intersect_pairs(c, r)


@pytest.mark.parametrize("curves,rays,msg", [
    (np.zeros((3, 4)), np.zeros((3, 8)), r"curves must have shape \(N, 4, 4\), got \(3, 4\)"),
    (np.zeros((3, 4, 3)), np.zeros((3, 8)), r"curves must have shape \(N, 4, 4\)"),
    (np.zeros((2, 4, 4)), np.zeros((2, 7)), r"rays must have shape \(N, 8\), got \(2, 7\)"),
    (np.zeros((2, 4, 4)), np.zeros(8), r"rays must have shape \(N, 8\), got \(8,\)"),
    (np.zeros((2, 4, 4)), np.zeros((3, 8)), r"curves has 2 rows but rays has 3"),
    ([[["a"] * 4] * 4], np.zeros((1, 8)), r"curves must be an array of real numbers"),
    (np.zeros((1, 4, 4)), [["x"] * 8], r"rays must be an array of real numbers"),
    (np.zeros((1, 4, 4), dtype=complex), np.zeros((1, 8)), r"curves .*complex"),
    (np.zeros((1, 4, 4)), np.array([[None] * 8]), r"rays must be an array of real numbers"),
    ([[1, 2], [3]], np.zeros((1, 8)), r"curves must be an array of (real )?numbers"),
])
def test_bad_arrays_name_the_argument(curves, rays, msg):
    with pytest.raises(ValueError, match=msg):
        hairline.intersect_pairs(curves, rays)


@pytest.mark.parametrize("kw,name", [
    (dict(solid="square"), "solid"), (dict(caps="half"), "caps"), (dict(query="some"), "query"),
    (dict(solid="round", caps="open"), "round"),
])
def test_bad_choices(kw, name):
    c, r = pairs()
    with pytest.raises(ValueError, match=name):
        hairline.intersect_pairs(c, r, **kw)


# --------------------------------------------------------------------------- #
# strands and bases
# --------------------------------------------------------------------------- #


def bezier_eval(seg, u):
    """Evaluate a (4, 4) segment row (x, y, z, r) at u."""
    b = np.array([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3])
    return b @ seg


def strand(n, seed=1):
    rng = np.random.default_rng(seed)
    pts = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    rad = rng.uniform(0.05, 0.1, size=n)
    return pts, rad


def test_catmull_rom_passes_through_the_vertices():
    pts, rad = strand(6)
    off = np.array([0, 6])
    segs, strand_of, idx = hairline.strands_to_segments(pts, rad, off, "catmull_rom")
    assert segs.shape == (5, 4, 4)
    assert strand_of.tolist() == [0] * 5 and idx.tolist() == list(range(5))
    for k in range(5):
        assert segs[k, 0, :3] == pytest.approx(pts[k], abs=1e-12)
        assert segs[k, 3, :3] == pytest.approx(pts[k + 1], abs=1e-12)
        assert segs[k, 0, 3] == pytest.approx(rad[k], abs=1e-12)
        assert segs[k, 3, 3] == pytest.approx(rad[k + 1], abs=1e-12)


def test_catmull_rom_interior_tangent():
    # Uniform Catmull-Rom: the tangent at V_k is (V_{k+1} - V_{k-1}) / 2, and p'(0) = 3 (P1 - P0).
    pts, rad = strand(5)
    segs = hairline.strands_to_segments(pts, rad, [0, 5], "catmull_rom").segments
    for k in range(1, 4):
        assert 3 * (segs[k, 1, :3] - segs[k, 0, :3]) == pytest.approx((pts[k + 1] - pts[k - 1]) / 2, abs=1e-12)


def test_bspline_matches_the_uniform_bspline():
    pts, rad = strand(7)
    segs = hairline.strands_to_segments(pts, rad, [0, 7], "bspline").segments
    assert segs.shape == (4, 4, 4)
    q = np.column_stack([pts, rad])
    for k in range(4):
        for u in (0.0, 0.3, 0.5, 0.9, 1.0):
            basis = np.array([(1 - u) ** 3, 3 * u**3 - 6 * u**2 + 4, -3 * u**3 + 3 * u**2 + 3 * u + 1, u**3]) / 6
            assert bezier_eval(segs[k], u) == pytest.approx(basis @ q[k : k + 4], abs=1e-12)


def test_linear_and_bezier_counts_and_values():
    pts, rad = strand(7)
    lin = hairline.strands_to_segments(pts, rad, [0, 3, 7], "linear")
    assert lin.segments.shape == (5, 4, 4)
    assert lin.strand_of_segment.tolist() == [0, 0, 1, 1, 1]
    assert lin.segment_index_in_strand.tolist() == [0, 1, 0, 1, 2]
    mid = bezier_eval(lin.segments[2], 0.25)
    assert mid[:3] == pytest.approx(0.75 * pts[3] + 0.25 * pts[4], abs=1e-12)
    assert mid[3] == pytest.approx(0.75 * rad[3] + 0.25 * rad[4], abs=1e-12)

    bez = hairline.strands_to_segments(pts, rad, [0, 7], "bezier")
    assert bez.segments.shape == (2, 4, 4)
    assert bez.segments[1, :, :3] == pytest.approx(pts[3:7])
    assert bez.segments[1, :, 3] == pytest.approx(rad[3:7])


def test_strands_object_accepted():
    class S:
        pass

    s = S()
    s.points, s.radii = strand(4)
    s.offsets = np.array([0, 4])
    s.basis = "bspline"
    assert hairline.strands_to_segments(s).segments.shape == (1, 4, 4)


@pytest.mark.parametrize("basis,n,words", [
    ("bspline", 3, "strand 1: a bspline strand needs at least 4 vertices, got 3"),
    ("bezier", 5, "strand 1: a bezier strand needs 3k+1 vertices"),
    ("linear", 1, "strand 1: a linear strand needs at least 2 vertices, got 1"),
    ("catmull_rom", 0, "strand 1: a catmull_rom strand needs at least 2 vertices, got 0"),
])
def test_short_strands_name_the_strand(basis, n, words):
    pts, rad = strand(4 + n)
    with pytest.raises(ValueError, match=words.replace("+", r"\+")):
        hairline.strands_to_segments(pts, rad, [0, 4, 4 + n], basis)


def test_strand_errors():
    pts, rad = strand(8)
    with pytest.raises(ValueError, match="unknown basis|basis must be"):
        hairline.strands_to_segments(pts, rad, [0, 8], "nurbs")
    with pytest.raises(ValueError, match=r"offsets\[0\]"):
        hairline.strands_to_segments(pts, rad, [1, 8], "linear")
    with pytest.raises(ValueError, match=r"offsets\[-1\]"):
        hairline.strands_to_segments(pts, rad, [0, 7], "linear")
    with pytest.raises(ValueError, match="non-decreasing"):
        hairline.strands_to_segments(pts, rad, [0, 5, 3, 8], "linear")
    with pytest.raises(ValueError, match="radii must have shape"):
        hairline.strands_to_segments(pts, rad[:-1], [0, 8], "linear")
    with pytest.raises(ValueError, match=r"points must have shape \(P, 3\)"):
        hairline.strands_to_segments(pts[:, :2], rad, [0, 8], "linear")
    with pytest.raises(ValueError, match="offsets must be an array of integers"):
        hairline.strands_to_segments(pts, rad, [0.0, 8.5], "linear")
    bad = pts.copy()
    bad[6, 2] = np.nan
    with pytest.raises(ValueError, match=r"strand 1, vertex 2 \(points\[6\]\)"):
        hairline.strands_to_segments(bad, rad, [0, 4, 8], "linear")


def test_negative_converted_radius_names_strand_and_segment():
    # Catmull-Rom overshoots: between two zero radii next to thick ones, r(u) dips below zero.
    pts, _ = strand(5)
    rad = np.array([1.0, 1.0, 0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=r"strand 0, segment 2: the radius r\(u\) is negative"):
        hairline.strands_to_segments(pts, rad, [0, 5], "catmull_rom")


def test_slides_width_to_radii():
    assert hairline.slides_width_to_radii([0.3, 0.3, 0.3, 0.3]).tolist() == pytest.approx([0.3, 0.1, 0.1, 0.3])
    w = np.arange(24, dtype=float).reshape(2, 3, 4)
    r = hairline.slides_width_to_radii(w)
    assert r.shape == (2, 3, 4)
    assert r[..., 1] == pytest.approx(w[..., 1] / 3)
    with pytest.raises(ValueError, match=r"w must have shape \(\.\.\., 4\)"):
        hairline.slides_width_to_radii([1.0, 2.0])
    # The slides' polynomial, evaluated directly, equals the Bernstein form with those radii.
    wv = np.array([0.2, 0.5, 0.1, 0.4])
    rv = hairline.slides_width_to_radii(wv)
    for u in (0.1, 0.5, 0.8):
        slides = wv[3] * u**3 + wv[2] * u**2 * (1 - u) + wv[1] * u * (1 - u) ** 2 + wv[0] * (1 - u) ** 3
        bern = np.array([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3]) @ rv
        assert bern == pytest.approx(slides, abs=1e-15)


def test_docstrings_state_the_conventions():
    doc = hairline.__doc__ + hairline.intersect_pairs.__doc__
    assert "RADIUS" in doc and "diameter" in doc.lower()
    assert "(ox, oy, oz, tmin, dx, dy, dz, tmax)" in doc
    assert "|d|" in doc and "inf" in doc


# --------------------------------------------------------------------------- #
# command line
# --------------------------------------------------------------------------- #


def run_cli(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "hairline.cli", *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=120
    )


@pytest.fixture
def files(tmp_path):
    c, r = pairs()
    np.save(tmp_path / "curves.npy", c)
    np.save(tmp_path / "rays.npy", r)
    return tmp_path


def test_cli_first(files):
    out = files / "hits.npy"
    p = run_cli("intersect", files / "curves.npy", files / "rays.npy", "-o", out, "--paired")
    assert p.returncode == 0, p.stderr
    h = np.load(out)
    assert h.shape == (2, 4) and h.dtype == np.float64
    assert h[0, 0] == pytest.approx(4.9, abs=1e-9)
    assert h[0, 1] == pytest.approx(0.6, abs=1e-6)
    assert h[:, 2].tolist() == [0, 1]
    assert h[:, 3].tolist() == [1, 0]
    assert h[1, 0] == INF


def test_cli_any_and_all_disc(files):
    out = files / "any.npy"
    p = run_cli("intersect", files / "curves.npy", files / "rays.npy", "-o", out, "--paired", "--solid", "disc",
                "--caps", "open", "--query", "any")
    assert p.returncode == 0, p.stderr
    a = np.load(out)
    assert a.dtype == bool and a.tolist() == [True, False]

    out = files / "all.npz"
    p = run_cli("intersect", files / "curves.npy", files / "rays.npy", "-o", out, "--paired", "--solid", "disc",
                "--query", "all")
    assert p.returncode == 0, p.stderr
    with np.load(out) as z:
        assert z["offsets"].tolist() == [0, 2, 2]
        assert z["t"] == pytest.approx([4.9, 5.1], abs=1e-9)
        assert z["entering"].tolist() == [True, False]
        assert z["normal"].shape == (2, 3)
        assert set(z.files) == {"offsets", "t", "u", "v", "normal", "entering"}
    assert not [f for f in os.listdir(files) if f.endswith(".tmp")]


def test_cli_bad_row_exits_2_and_writes_nothing(files):
    c, r = pairs()
    r[1, 3] = np.nan  # NaN tmin in row 1
    np.save(files / "bad.npy", r)
    out = files / "hits.npy"
    p = run_cli("intersect", files / "curves.npy", files / "bad.npy", "-o", out, "--paired")
    assert p.returncode == 2
    assert "rays[1]" in p.stderr and "bad.npy" in p.stderr
    assert not out.exists()
    assert not [f for f in os.listdir(files) if f.endswith(".tmp")]

    # An existing output survives a failed run untouched.
    out.write_bytes(b"keep me")
    c[0, 1, 0] = np.nan
    np.save(files / "badc.npy", c)
    p = run_cli("intersect", files / "badc.npy", files / "rays.npy", "-o", out, "--paired")
    assert p.returncode == 2
    assert "curves[0]" in p.stderr and "badc.npy" in p.stderr
    assert out.read_bytes() == b"keep me"


@pytest.mark.parametrize("case", ["missing", "not_npy", "wrong_shape", "mismatch", "unpaired", "no_dir", "round_open"])
def test_cli_errors(files, case):
    c, r = pairs()
    curves, rays, out = files / "curves.npy", files / "rays.npy", files / "hits.npy"
    extra = ["--paired"]
    expect = None
    if case == "missing":
        curves = files / "nope.npy"
        expect = "nope.npy"
    elif case == "not_npy":
        (files / "text.npy").write_text("hello")
        rays = files / "text.npy"
        expect = "text.npy"
    elif case == "wrong_shape":
        np.save(files / "flat.npy", c.reshape(2, 16))
        curves = files / "flat.npy"
        expect = "(N, 4, 4)"
    elif case == "mismatch":
        np.save(files / "one.npy", r[:1])
        rays = files / "one.npy"
        expect = "rows"
    elif case == "unpaired":
        extra = []
        expect = "scene"
    elif case == "no_dir":
        out = files / "missing_dir" / "hits.npy"
        expect = "missing_dir"
    elif case == "round_open":
        extra = ["--paired", "--caps", "open"]
        expect = "disc"
    p = run_cli("intersect", curves, rays, "-o", out, *extra)
    assert p.returncode == 2, p.stdout + p.stderr
    assert expect in p.stderr
    assert "Traceback" not in p.stderr
    assert not out.exists()


def test_cli_help_documents_the_layouts():
    p = run_cli("intersect", "--help")
    assert p.returncode == 0
    for words in ("t, u, segment, hit", "offsets", ".npz", "RADIUS", "--paired"):
        assert words in p.stdout


def test_cli_console_script_entry_point():
    from hairline.cli import main

    assert main(["intersect", "--paired"]) == 2  # argparse's missing-argument error
    assert main([]) == 2
    assert main(["bench-nonexistent"]) == 2
