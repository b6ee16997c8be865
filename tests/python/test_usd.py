"""Tests for hairline.io.load_usd (USD BasisCurves through usd-core): every basis and wrap
against the curves evaluated from USD's own definitions (not the loader's conversion matrices),
widths in every interpolation, transforms, prim selection, and broken stages."""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

pxr = pytest.importorskip("pxr", reason="usd-core is not installed (scripts/install-deps.sh installs it)")
from pxr import Gf, Usd, UsdGeom, Vt  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
try:
    from hairline import io as hio
except ImportError:  # the compiled core may not be built: io.py only needs numpy
    _spec = importlib.util.spec_from_file_location("hairline_io_standalone_usd", ROOT / "python" / "hairline" / "io.py")
    hio = importlib.util.module_from_spec(_spec)
    sys.modules[_spec.name] = hio
    _spec.loader.exec_module(hio)


# --- USD's curves, evaluated from their definitions -------------------------------------------

def _bezier(w, t):
    s = 1.0 - t
    return s**3 * w[0] + 3 * s * s * t * w[1] + 3 * s * t * t * w[2] + t**3 * w[3]


def _bspline(w, t):
    return ((1 - t) ** 3 * w[0] + (3 * t**3 - 6 * t**2 + 4) * w[1] + (-3 * t**3 + 3 * t**2 + 3 * t + 1) * w[2]
            + t**3 * w[3]) / 6.0


def _catmull_rom(w, t):
    return 0.5 * (2 * w[1] + (w[2] - w[0]) * t + (2 * w[0] - 5 * w[1] + 4 * w[2] - w[3]) * t**2
                  + (-w[0] + 3 * w[1] - 3 * w[2] + w[3]) * t**3)


def usd_curve_samples(P, kind, basis, wrap, ts):
    """Points of one USD curve (control points P, (n, k)) at parameters ts of each segment, in
    segment order: (segments, len(ts), k)."""
    P = np.asarray(P, float)
    n = len(P)
    if kind == "linear":
        m = n if wrap == "periodic" else n - 1
        return np.array([[P[i] + t * (P[(i + 1) % n] - P[i]) for t in ts] for i in range(m)])
    if basis == "bezier":
        m = n // 3 if wrap == "periodic" else (n - 1) // 3
        return np.array([[_bezier([P[(3 * i + k) % n] for k in range(4)], t) for t in ts] for i in range(m)])
    f = _bspline if basis == "bspline" else _catmull_rom
    if wrap == "pinned":
        P = np.concatenate([2 * P[:1] - P[1:2], P, 2 * P[-1:] - P[-2:-1]])
        n = len(P)
        wrap = "nonperiodic"
    m = n if wrap == "periodic" else n - 3
    return np.array([[f([P[(i + k) % n] for k in range(4)], t) for t in ts] for i in range(m)])


def strand_samples(strands, s, ts):
    """Points (x, y, z, radius) of loaded Bezier strand s at ts of each segment."""
    a, b = strands.offsets[s], strands.offsets[s + 1]
    V = np.concatenate([strands.points[a:b], strands.radii[a:b, None]], axis=1)
    m = (b - a - 1) // 3
    return np.array([[_bezier(V[3 * i:3 * i + 4], t) for t in ts] for i in range(m)])


TS = np.linspace(0.0, 1.0, 7)


def write_curves(path, curves, xform=None):
    """A stage with one BasisCurves prim per entry of curves: dicts of kind, basis, wrap,
    counts, points, and optionally widths + interp, purpose, visibility, name."""
    st = Usd.Stage.CreateNew(str(path))
    parent = "/World"
    x = UsdGeom.Xform.Define(st, parent)
    if xform is not None:
        x.AddTransformOp().Set(Gf.Matrix4d(*np.asarray(xform, float).reshape(-1).tolist()))
    for i, c in enumerate(curves):
        bc = UsdGeom.BasisCurves.Define(st, f"{parent}/{c.get('name', f'c{i}')}")
        bc.CreateTypeAttr(c.get("kind", "cubic"))
        bc.CreateBasisAttr(c.get("basis", "bezier"))
        bc.CreateWrapAttr(c.get("wrap", "nonperiodic"))
        bc.CreateCurveVertexCountsAttr(Vt.IntArray([int(n) for n in c["counts"]]))
        bc.CreatePointsAttr(Vt.Vec3fArray([Gf.Vec3f(*map(float, p)) for p in c["points"]]))
        if "widths" in c:
            bc.CreateWidthsAttr(Vt.FloatArray([float(w) for w in c["widths"]]))
            bc.SetWidthsInterpolation(c.get("interp", "vertex"))
        if "purpose" in c:
            UsdGeom.Imageable(bc.GetPrim()).CreatePurposeAttr(c["purpose"])
        if c.get("invisible"):
            UsdGeom.Imageable(bc.GetPrim()).MakeInvisible()
    st.GetRootLayer().Save()
    return path


def f32(a):
    return np.asarray(a, np.float32).astype(np.float64)  # what a point3f / float attribute holds


CASES = [  # kind, basis, wrap, counts
    ("cubic", "bezier", "nonperiodic", [4, 7]),
    ("cubic", "bezier", "periodic", [6]),
    ("cubic", "bspline", "nonperiodic", [4, 6]),
    ("cubic", "bspline", "pinned", [2, 5]),
    ("cubic", "bspline", "periodic", [5]),
    ("cubic", "catmullRom", "nonperiodic", [5]),
    ("cubic", "catmullRom", "pinned", [3, 4]),
    ("cubic", "catmullRom", "periodic", [4]),
    ("linear", "bezier", "nonperiodic", [2, 5]),
    ("linear", "bezier", "periodic", [3]),
]


@pytest.mark.parametrize("kind,basis,wrap,counts", CASES)
def test_every_basis_and_wrap_matches_usds_definition(tmp_path, kind, basis, wrap, counts):
    rng = np.random.default_rng(len(counts) * 7 + sum(counts))
    n = sum(counts)
    P = f32(rng.normal(size=(n, 3)))
    W = f32(rng.uniform(0.5, 1.0, size=n))  # vertex widths: convex enough for every basis
    path = write_curves(tmp_path / "c.usda", [dict(kind=kind, basis=basis, wrap=wrap, counts=counts, points=P, widths=W)])
    s = hio.load_usd(path)
    assert s.basis == "bezier" and s.n_strands == len(counts)
    start = 0
    for k, c in enumerate(counts):
        V = np.concatenate([P[start:start + c], 0.5 * W[start:start + c, None]], axis=1)
        want = usd_curve_samples(V, kind, basis, wrap, TS)
        got = strand_samples(s, k, TS)
        assert got.shape == want.shape
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
        start += c
    if wrap == "pinned":  # USD: a pinned curve runs through its first and last points
        np.testing.assert_allclose(s.points[0], P[0], atol=1e-12)
        np.testing.assert_allclose(s.points[s.offsets[1] - 1], P[counts[0] - 1], atol=1e-12)


def test_widths_in_every_interpolation(tmp_path):
    P = f32([[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0], [4, 0, 0], [5, 0, 1], [6, 0, 1]])
    base = dict(kind="cubic", basis="bezier", counts=[7], points=P)  # two segments
    for interp, widths, at_ends in [
        ("constant", [0.4], [0.2, 0.2, 0.2]),
        ("uniform", [0.6], [0.3, 0.3, 0.3]),
        ("varying", [0.2, 0.6, 0.4], [0.1, 0.3, 0.2]),
        ("vertex", [0.2, 0.4, 0.4, 0.6, 0.8, 0.8, 0.4], [0.1, 0.3, 0.2]),
    ]:
        path = write_curves(tmp_path / f"{interp}.usda", [dict(base, widths=widths, interp=interp)])
        s = hio.load_usd(path)
        np.testing.assert_allclose(s.radii[[0, 3, 6]], f32(at_ends), atol=1e-7, err_msg=interp)
        if interp == "varying":  # linear in u along each segment
            np.testing.assert_allclose(strand_samples(s, 0, [0.25])[0, 0, 3], 0.75 * 0.1 + 0.25 * 0.3, atol=1e-7)
    # varying on a periodic linear curve: one value per segment, the last segment back to the first
    path = write_curves(tmp_path / "pv.usda", [dict(kind="linear", wrap="periodic", counts=[3], points=P[:3],
                                                   widths=[0.2, 0.4, 0.6], interp="varying")])
    s = hio.load_usd(path)
    np.testing.assert_allclose(strand_samples(s, 0, [0.5])[:, 0, 3], f32([0.15, 0.25, 0.2]), atol=1e-7)
    # no widths: radius 0.5
    s = hio.load_usd(write_curves(tmp_path / "nw.usda", [base]))
    assert np.all(s.radii == 0.5)


def test_world_transform_and_width_scale(tmp_path):
    P = f32([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]])
    # a rotation about z by 30 degrees, a uniform scale of 2 and a translation, composed by USD
    m = Gf.Matrix4d().SetRotate(Gf.Rotation(Gf.Vec3d(0, 0, 1), 30.0)) * Gf.Matrix4d().SetScale(2.0)
    m = m * Gf.Matrix4d().SetTranslate(Gf.Vec3d(10.0, -5.0, 1.0))
    path = write_curves(tmp_path / "x.usda", [dict(counts=[4], points=P, widths=[0.1] * 4)], xform=np.array(m))
    s = hio.load_usd(path)
    want = np.array([list(m.Transform(Gf.Vec3d(*p))) for p in P])  # USD applies its own matrix
    np.testing.assert_allclose(s.points, want, atol=1e-12)
    np.testing.assert_allclose(s.radii, f32([0.1] * 4), atol=1e-7)  # 0.05 radius, doubled


def test_prims_selected_and_unrendered_ones_left_out(tmp_path):
    P = f32([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]])
    path = write_curves(tmp_path / "p.usda", [
        dict(name="hair", counts=[4], points=P),
        dict(name="guides", counts=[4], points=P + 1, purpose="guide"),
        dict(name="hidden", counts=[4], points=P + 2, invisible=True),
        dict(name="more", counts=[4, 4], points=np.concatenate([P + 3, P + 4])),
    ])
    assert hio.load_usd(path).n_strands == 3
    one = hio.load_usd(path, prim="/World/more")
    assert one.n_strands == 2
    np.testing.assert_allclose(one.points[0], P[0] + 3)
    assert hio.load(path).n_strands == 3  # by extension


def test_scene_from_a_usd_file_traces(tmp_path):
    hairline = pytest.importorskip("hairline._core", reason="the compiled core is not built")
    import hairline as hl

    P = f32([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]])
    path = write_curves(tmp_path / "s.usda", [dict(counts=[4], points=P, widths=[0.5] * 4)])
    scene = hl.Scene.load(path)
    hits = scene.intersect(np.array([[1.5, 5.0, 0.0, 0.0, 0.0, -1.0, 0.0, np.inf]]))
    np.testing.assert_allclose(hits.t, [4.75], atol=1e-12)


def raises_for(path, *more):
    import re
    return pytest.raises(ValueError, match=re.compile(re.escape(Path(path).name) + "".join(".*" + m for m in more), re.S))


def test_broken_stages_name_the_file_prim_and_fault(tmp_path):
    P = f32([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1], [2, 2, 2]])
    cases = {
        "sum": (dict(counts=[4, 2], points=P), "sum to 6 but there are 5 points"),
        "bezier": (dict(counts=[5], points=P), "curve 0 has 5 points; needs 3n\\+1"),
        "bspline": (dict(basis="bspline", counts=[3, 2], points=P), "curve 0 has 3 points; needs >= 4"),
        "widths": (dict(counts=[4], points=P[:4], widths=[0.1, 0.2]), "2 vertex widths for 4 points"),
        "uniform": (dict(counts=[4], points=P[:4], widths=[0.1, 0.2], interp="uniform"), "2 uniform widths for 1 curves"),
        "negative": (dict(counts=[4], points=P[:4], widths=[0.1, -0.2, 0.1, 0.1]), "width 1 is -0.2"),
        "nan": (dict(counts=[4], points=[[0, 0, 0], [1, np.nan, 0], [1, 1, 0], [0, 1, 1]]), "point 1 is not finite"),
        "cr_negative": (dict(basis="catmullRom", counts=[4], points=P[:4], widths=[4.0, 0.0, 0.0, 4.0]),
                        "control radius of its exact conversion is negative"),
    }
    for name, (c, msg) in cases.items():
        path = write_curves(tmp_path / f"{name}.usda", [dict(c, name="bad")])
        with raises_for(path, "/World/bad", msg):
            hio.load_usd(path)
    # no curves at all, a prim path that is not there
    st = Usd.Stage.CreateNew(str(tmp_path / "empty.usda"))
    UsdGeom.Xform.Define(st, "/World")
    st.GetRootLayer().Save()
    with raises_for(tmp_path / "empty.usda", "no BasisCurves prim"):
        hio.load_usd(tmp_path / "empty.usda")
    good = write_curves(tmp_path / "good.usda", [dict(counts=[4], points=P[:4])])
    with raises_for(good, "no prim at '/World/nothing'"):
        hio.load_usd(good, prim="/World/nothing")
    # a truncated text stage and bytes that are no USD at all
    text = Path(good).read_text()
    (tmp_path / "cut.usda").write_text(text[: len(text) // 2])
    with raises_for(tmp_path / "cut.usda", "not a readable USD stage"):
        hio.load_usd(tmp_path / "cut.usda")
    (tmp_path / "junk.usdc").write_bytes(b"\x00\x01garbage" * 50)
    with raises_for(tmp_path / "junk.usdc", "not a readable USD stage"):
        hio.load_usd(tmp_path / "junk.usdc")
    with pytest.raises(OSError):
        hio.load_usd(tmp_path / "missing.usda")
