"""Tests for hairline.io on the real hair files in shared/data and on broken copies."""

import importlib.util
import os
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from shared_data import find_data, needs

ROOT = Path(__file__).resolve().parents[2]

try:
    from hairline import io as hio
except ImportError:
    # The compiled core may not be built yet: io.py only needs numpy, load it by path.
    _spec = importlib.util.spec_from_file_location("hairline_io_standalone", ROOT / "python" / "hairline" / "io.py")
    hio = importlib.util.module_from_spec(_spec)
    sys.modules[_spec.name] = hio
    _spec.loader.exec_module(hio)


DATA = find_data("straight.hair")
needs_data = needs(DATA)


def raises_for(path, *more):
    """pytest.raises(ValueError) whose message names the file (and optional fragments)."""
    pat = re.escape(Path(path).name) + "".join(".*" + m for m in more)
    return pytest.raises(ValueError, match=re.compile(pat, re.S))


def broken(tmp_path, src, data, name=None):
    p = tmp_path / (name or ("broken_" + Path(src).name))
    p.write_bytes(data)
    return p


@pytest.fixture(scope="module")
def straight():
    return hio.load_hair(DATA / "straight.hair")


# --------------------------------------------------------------------------- #
# real files
# --------------------------------------------------------------------------- #


@needs_data
def test_straight_hair(straight):
    s = straight
    assert (s.n_strands, s.n_points) == (10_000, 160_000)
    assert np.all(s.counts == 16)  # 15 default segments, no segments array
    assert s.points.dtype == np.float64 and s.offsets.dtype == np.int64
    ext = s.points.max(0) - s.points.min(0)
    np.testing.assert_allclose(ext, [63.4, 58.0, 86.4], atol=1.0)
    np.testing.assert_allclose(s.radii, 0.05, rtol=1e-6)  # default thickness 0.1 is a diameter
    # Segments are about 4 long inside strands.
    seg = np.linalg.norm(np.diff(s.points.reshape(-1, 16, 3), axis=1), axis=2)
    assert 3.0 < np.median(seg) < 5.0
    assert s.basis == "catmull_rom" and s.source.endswith("straight.hair")


@needs_data
def test_bangs_hair():
    s = hio.load(DATA / "bangs_100.hair", basis="linear")
    assert (s.n_strands, s.n_points) == (100, 1165)
    assert s.basis == "linear"
    assert np.all(s.radii == 0.5)  # no thickness array: default 1.0 -> radius 0.5
    assert s.counts.min() >= 5 and s.counts.sum() == 1165


@needs_data
def test_curly_ply():
    s = hio.load(DATA / "curly_100.ply")
    assert (s.n_strands, s.n_points) == (100, 2528)
    assert np.all(s.radii == 0.5)  # no radius property: default_radius
    ext = s.points.max(0) - s.points.min(0)
    assert np.all(ext > 100) and np.all(ext < 300)
    s2 = hio.load_ply(DATA / "curly_100.ply", default_radius=0.01)
    assert np.all(s2.radii == 0.01)


# --------------------------------------------------------------------------- #
# PLY variants built from the real file's data
# --------------------------------------------------------------------------- #


def _curly_parts():
    """Decode curly_100.ply independently of the loader (its layout is fixed)."""
    b = (DATA / "curly_100.ply").read_bytes()
    h = b.index(b"end_header\n") + len(b"end_header\n")
    v = np.frombuffer(b, [("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("r", "u1"), ("g", "u1"), ("b", "u1")], 2528, h)
    o = h + 2528 * 15
    nsegs = np.frombuffer(b, "<u2", 100, o)
    edges = np.frombuffer(b, "<i4", 2428 * 2, o + 200).reshape(-1, 2)
    xyz = np.stack([v["x"], v["y"], v["z"]], 1)
    return xyz, nsegs, edges


def write_ply(path, fmt, xyz, nsegs=None, edges=None, radius=None, width=None):
    e = {"ascii": "", "binary_little_endian": "<", "binary_big_endian": ">"}[fmt]
    head = ["ply", f"format {fmt} 1.0", "comment test", f"element vertex {len(xyz)}",
            "property float x", "property float y", "property float z"]  # fmt: skip
    vf = [("x", e + "f4"), ("y", e + "f4"), ("z", e + "f4")]
    extra = []
    if radius is not None:
        head.append("property float radius")
        vf.append(("radius", e + "f4"))
        extra.append(radius)
    if width is not None:
        head.append("property double width")
        vf.append(("width", e + "f8"))
        extra.append(width)
    elems = []
    if nsegs is not None:
        head += [f"element strand {len(nsegs)}", "property ushort nsegs"]
    if edges is not None:
        head += [f"element edge {len(edges)}", "property int vertex1", "property int vertex2"]
    head.append("end_header")
    out = ("\n".join(head) + "\n").encode()
    if fmt == "ascii":
        cols = np.column_stack([xyz] + [np.asarray(c)[:, None] for c in extra])
        rows = [" ".join(repr(float(x)) for x in r) for r in cols]
        if nsegs is not None:
            rows += [str(int(n)) for n in nsegs]
        if edges is not None:
            rows += [f"{a} {b}" for a, b in edges]
        return Path(path).write_bytes(out + ("\n".join(rows) + "\n").encode()) and Path(path)
    va = np.zeros(len(xyz), vf)
    va["x"], va["y"], va["z"] = xyz.T
    for (n, _), c in zip(vf[3:], extra):
        va[n] = c
    elems.append(va.tobytes())
    if nsegs is not None:
        elems.append(np.asarray(nsegs).astype(e + "u2").tobytes())
    if edges is not None:
        elems.append(np.asarray(edges).astype(e + "i4").tobytes())
    Path(path).write_bytes(out + b"".join(elems))
    return Path(path)


@needs_data
@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
@pytest.mark.parametrize("layout", ["both", "strand_only", "edge_only"])
def test_ply_formats_and_layouts(tmp_path, fmt, layout):
    ref = hio.load_ply(DATA / "curly_100.ply")
    xyz, nsegs, edges = _curly_parts()
    p = write_ply(
        tmp_path / "c.ply",
        fmt,
        xyz,
        nsegs=None if layout == "edge_only" else nsegs,
        edges=None if layout == "strand_only" else edges,
    )
    s = hio.load_ply(p)
    np.testing.assert_array_equal(s.offsets, ref.offsets)
    np.testing.assert_array_equal(s.points, ref.points)


@needs_data
def test_ply_edges_out_of_order_and_radius_props(tmp_path):
    ref = hio.load_ply(DATA / "curly_100.ply")
    xyz, nsegs, edges = _curly_parts()
    rng = np.random.default_rng(1)
    shuffled = edges[rng.permutation(len(edges))]
    r = np.linspace(0.1, 0.2, len(xyz)).astype(np.float32)
    s = hio.load_ply(write_ply(tmp_path / "e.ply", "binary_little_endian", xyz, edges=shuffled, radius=r))
    np.testing.assert_array_equal(s.offsets, ref.offsets)
    np.testing.assert_array_equal(s.points, ref.points)
    np.testing.assert_array_equal(s.radii, r.astype(np.float64))
    # width is a diameter
    s = hio.load_ply(write_ply(tmp_path / "w.ply", "ascii", xyz, nsegs=nsegs, width=np.full(len(xyz), 0.3)))
    np.testing.assert_allclose(s.radii, 0.15)


def test_ply_list_properties(tmp_path):
    # A strand element with a vertex index list (variable length) plus an unrelated face list.
    txt = (
        "ply\nformat ascii 1.0\nelement vertex 7\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\n"
        "element strand 2\nproperty list uchar int vertex_indices\nproperty float radius\nend_header\n"
        "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n3 1 0\n"
        "3 0 1 2\n"
        "3 2 1 0 0.25\n4 3 4 5 6 0.5\n"
    )
    p = tmp_path / "lists.ply"
    p.write_text(txt)
    s = hio.load_ply(p, basis="linear")
    np.testing.assert_array_equal(s.offsets, [0, 3, 7])
    np.testing.assert_array_equal(s.points[:3, 0], [2, 1, 0])
    np.testing.assert_array_equal(s.radii, [0.25] * 3 + [0.5] * 4)
    # the same, binary with variable-length lists
    b = (
        b"ply\nformat binary_big_endian 1.0\nelement vertex 7\nproperty double x\nproperty double y\n"
        b"property double z\nelement strand 2\nproperty list uchar int vertex_indices\nend_header\n"
    )
    b += np.arange(21, dtype=">f8").tobytes()
    b += bytes([3]) + np.array([2, 1, 0], ">i4").tobytes() + bytes([4]) + np.array([3, 4, 5, 6], ">i4").tobytes()
    p = tmp_path / "lists_bin.ply"
    p.write_bytes(b)
    s = hio.load_ply(p)
    np.testing.assert_array_equal(s.points[0], [6, 7, 8])
    np.testing.assert_array_equal(s.offsets, [0, 3, 7])
    with raises_for(p, "truncated"):
        hio.load_ply(broken(tmp_path, p, b[:-3]))


# --------------------------------------------------------------------------- #
# round trips
# --------------------------------------------------------------------------- #


@needs_data
def test_save_hair_roundtrip(tmp_path, straight):
    p = tmp_path / "out.hair"
    hio.save_hair(p, straight)
    s = hio.load_hair(p)
    np.testing.assert_array_equal(s.points, straight.points)  # came from float32: exact
    np.testing.assert_array_equal(s.radii, straight.radii)
    np.testing.assert_array_equal(s.offsets, straight.offsets)
    assert sorted(os.listdir(tmp_path)) == ["out.hair"]  # no temp file left


def test_save_hair_roundtrip_generated(tmp_path):
    g = hio.generate_head(200, 6, seed=3, basis="catmull_rom")
    p = tmp_path / "g.hair"
    hio.save_hair(p, g)
    s = hio.load(p)
    np.testing.assert_array_equal(s.offsets, g.offsets)
    np.testing.assert_allclose(s.points, g.points, rtol=1e-6, atol=1e-5)
    np.testing.assert_allclose(s.radii, g.radii, rtol=1e-6, atol=1e-8)


def test_save_npz_roundtrip(tmp_path):
    g = hio.generate_head(300, 5, seed=7)
    p = tmp_path / "g.npz"
    hio.save_npz(p, g)
    s = hio.load(p)
    assert s.basis == g.basis == "bspline"
    for k in ("points", "radii", "offsets"):
        np.testing.assert_array_equal(getattr(s, k), getattr(g, k))
    assert sorted(os.listdir(tmp_path)) == ["g.npz"]


def test_save_hair_rejects(tmp_path):
    p = tmp_path / "x.hair"
    with pytest.raises(ValueError, match="bspline"):
        hio.save_hair(p, hio.generate_head(10, 3))
    n = 65537
    long_strand = hio.Strands(np.zeros((n, 3)), np.zeros(n), np.array([0, n]), "linear")
    with pytest.raises(ValueError, match="strand 0 has 65537"):
        hio.save_hair(p, long_strand)
    ok = hio.Strands(np.zeros((65536, 3)), np.zeros(65536), np.array([0, 65536]), "linear")
    hio.save_hair(p, ok)
    assert hio.load_hair(p).n_points == 65536
    assert not p.with_suffix(".tmp").exists()


def test_writer_is_atomic(tmp_path, monkeypatch):
    p = tmp_path / "keep.hair"
    a = hio.Strands(np.zeros((2, 3)), np.ones(2), np.array([0, 2]), "linear")
    hio.save_hair(p, a)
    before = p.read_bytes()

    def boom(*args):
        raise OSError("disk full")

    monkeypatch.setattr(hio.os, "replace", boom)
    b = hio.generate_head(50, 4, basis="linear")
    with pytest.raises(OSError):
        hio.save_hair(p, b)
    with pytest.raises(OSError):
        hio.save_npz(tmp_path / "new.npz", b)
    assert p.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["keep.hair"]


# --------------------------------------------------------------------------- #
# pbrt, mitsuba, npy
# --------------------------------------------------------------------------- #

PBRT = """# a pbrt-v4 scene with two curves
LookAt 0 0 10  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
WorldBegin
AttributeBegin
  Material "hair" "float eumelanin" 1.3   # comment "with quotes"
  Shape "trianglemesh" "point3 P" [ 0 0 0 1 0 0 0 1 0 ] "integer indices" [ 0 1 2 ]
  Shape "curve" "point3 P" [ 0 0 0  1 0 0  2 0 0  3 0 0 ] "float width0" [ 0.2 ] "float width1" 0.0
     "string type" [ "cylinder" ]
  Shape "curve" "string basis" "bezier" "point3 P" [ 0 1 0  1 1 0  2 1 0  3 1 0  4 1 0  5 1 0  6 1 0 ]
     "float width" [ 0.1 ] "integer degree" [ 3 ] "integer splitdepth" 3
AttributeEnd
"""


def test_pbrt(tmp_path):
    p = tmp_path / "scene.pbrt"
    p.write_text(PBRT)
    s = hio.load(p)
    assert s.basis == "bezier"
    np.testing.assert_array_equal(s.offsets, [0, 4, 11])
    np.testing.assert_allclose(s.radii[:4], [0.1, 2 / 30, 1 / 30, 0.0])  # width -> radius, linear
    np.testing.assert_allclose(s.radii[4:], 0.05)
    np.testing.assert_array_equal(s.points[4:, 1], 1.0)


def test_pbrt_bspline_and_mixed(tmp_path):
    p = tmp_path / "b.pbrt"
    p.write_text('Shape "curve" "string basis" "bspline" "point3 P" [0 0 0 1 0 0 2 1 0 3 0 0 4 0 0] "float width" 1\n')
    s = hio.load_pbrt(p)
    assert s.basis == "bspline" and s.n_points == 5
    np.testing.assert_allclose(s.radii, 0.5)
    p.write_text(
        p.read_text() + 'Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0]\n'
    )
    m = hio.load_pbrt(p)  # mixed: the bspline is converted exactly to bezier (2 segments)
    assert m.basis == "bezier"
    np.testing.assert_array_equal(m.counts, [7, 4])
    # first bezier point = (P0 + 4 P1 + P2) / 6
    np.testing.assert_allclose(m.points[0], [1.0, 1 / 6, 0.0])


@pytest.mark.parametrize(
    "body, what",
    [
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0] "integer degree" 2', "degree 2"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0] "integer degree" 2', "degree 2"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0 4 0 0]', "3k\\+1"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 x]', "unparsable number 'x'"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 nan]', "not finite"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0] "float width" -1', "width"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0', "never closed"),
        ('Shape "curve" "point3 P" [0 0 0 1 0 0 2 0 0 3 0]', "multiple of 3"),
        ('Shape "curve" "string basis" "hermite" "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0]', "basis"),
        ('Shape "sphere" "float radius" 1', "no Shape"),
        ('Shape "curve" "point3 P [0 0 0]', "unterminated"),
        ('Shape "curve" "float width" 1', "no .point3 P"),
    ],
)
def test_pbrt_rejects(tmp_path, body, what):
    p = tmp_path / "bad.pbrt"
    p.write_text("WorldBegin\n\n" + body + "\n")
    with raises_for(p, what):
        hio.load_pbrt(p)


def test_pbrt_line_numbers(tmp_path):
    p = tmp_path / "lines.pbrt"
    p.write_text('WorldBegin\n# c\n\nShape "curve"\n "point3 P" [0 0 0 1 0 0 2 0 0 3 0 0 4 0 0]\n')
    with raises_for(p, "line 4"):
        hio.load_pbrt(p)


MITSUBA = """# x y z radius
0 0 0 0.1
1 0 0 0.1
2 0 0 0.05
3 0 0 0.0


0 1 0 0.2
# comment inside a curve
1 1 0 0.2
2 1 0 0.2
3 1 0 0.2
4 1 0 0.2
"""


def test_mitsuba(tmp_path):
    p = tmp_path / "curves.txt"
    p.write_text(MITSUBA)
    s = hio.load(p)
    assert s.basis == "bspline"
    np.testing.assert_array_equal(s.offsets, [0, 4, 9])
    np.testing.assert_allclose(s.radii[:4], [0.1, 0.1, 0.05, 0.0])  # radii, not halved
    s = hio.load_mitsuba(p, basis="linear")
    assert s.basis == "linear"


@pytest.mark.parametrize(
    "text, what",
    [
        ("0 0 0 0.1\n1 0 0 0.1\n2 0 0\n3 0 0 0.1\n", "line 3.*4 numbers"),
        ("0 0 0 0.1\n1 0 0 zero\n2 0 0 0.1\n3 0 0 0.1\n", "line 2.*unparsable"),
        ("0 0 0 0.1\n1 0 0 0.1\n2 0 0 0.1\n3 0 0 -0.1\n", "line 4.*negative"),
        ("0 0 0 0.1\n1 0 0 inf\n2 0 0 0.1\n3 0 0 0.1\n", "line 2.*non-finite"),
        ("0 0 0 0.1\n1 0 0 0.1\n2 0 0 0.1\n3 0 0 0.1\n\n5 5 5 1\n", "line 6.*curve 1 has 1"),
        ("\x00\xff garbage \x01\n", ""),
        ("# nothing\n\n", "no control points"),
        ("hello world this is not hair\n", "line 1"),
    ],
)
def test_mitsuba_rejects(tmp_path, text, what):
    p = tmp_path / "bad_curves.txt"
    p.write_bytes(text.encode("latin-1"))
    with raises_for(p, what):
        hio.load_mitsuba(p)


def test_npy(tmp_path):
    rng = np.random.default_rng(0)
    seg = rng.normal(size=(5, 4, 4))
    seg[:, :, 3] = np.abs(seg[:, :, 3])
    p = tmp_path / "segs.npy"
    np.save(p, seg)
    s = hio.load(p)
    assert s.basis == "bezier" and s.n_strands == 5 and s.n_segments == 5
    np.testing.assert_array_equal(s.points.reshape(5, 4, 3), seg[:, :, :3])
    np.testing.assert_array_equal(s.radii.reshape(5, 4), seg[:, :, 3])
    data = p.read_bytes()
    for cut in (3, 20, 100, len(data) - 1):
        with raises_for(p):
            hio.load_npy(broken(tmp_path, p, data[:cut], "broken_segs.npy"))
    for bad, what in ((np.zeros((5, 3, 4)), "shape"), (np.full((2, 4, 4), np.nan), "segment 0"),
                      (-np.ones((2, 4, 4)), "negative")):  # fmt: skip
        np.save(tmp_path / "bad.npy", bad)
        with raises_for(tmp_path / "bad.npy", what):
            hio.load_npy(tmp_path / "bad.npy")


def test_npz_rejects(tmp_path):
    g = hio.generate_furball(20, 3)
    p = tmp_path / "f.npz"
    hio.save_npz(p, g)
    data = p.read_bytes()
    for cut in (10, len(data) // 2, len(data) - 30):
        with raises_for(p):
            hio.load(broken(tmp_path, p, data[:cut], "broken_f.npz"))
    np.savez(tmp_path / "m.npz", points=g.points, radii=g.radii)
    with raises_for(tmp_path / "m.npz", "missing"):
        hio.load(tmp_path / "m.npz")
    np.savez(tmp_path / "o.npz", points=g.points, radii=g.radii, offsets=g.offsets[::-1].copy(), basis="bspline")
    with raises_for(tmp_path / "o.npz", "offsets"):
        hio.load(tmp_path / "o.npz")


def test_load_unknown_extension(tmp_path):
    p = tmp_path / "x.obj"
    p.write_text("v 0 0 0\n")
    with raises_for(p, "extension"):
        hio.load(p)


# --------------------------------------------------------------------------- #
# broken HAIR files
# --------------------------------------------------------------------------- #


@needs_data
@pytest.mark.parametrize("cut", [0, 3, 4, 60, 127, 129, 200, 327, 328, 329, 5000, 14307])
def test_hair_truncated_bangs(tmp_path, cut):
    # bangs_100.hair: header 0..127, segments 128..327, points 328..14307
    data = (DATA / "bangs_100.hair").read_bytes()
    p = broken(tmp_path, "bangs_100.hair", data[:cut])
    with raises_for(p, "short header|truncated"):
        hio.load_hair(p)


@needs_data
@pytest.mark.parametrize("cut", [128, 1000, 1920128, 3840127])
def test_hair_truncated_straight(tmp_path, cut):
    data = (DATA / "straight.hair").read_bytes()[:cut]  # inside points, inside colours
    p = broken(tmp_path, "straight.hair", data)
    with raises_for(p, "truncated"):
        hio.load_hair(p)


def _patch(data, offset, dtype, value):
    b = bytearray(data)
    v = np.array([value], dtype=dtype).tobytes()
    b[offset : offset + len(v)] = v
    return bytes(b)


@needs_data
@pytest.mark.parametrize(
    "offset, dtype, value, what",
    [
        (0, "S4", b"HAIX", "magic"),
        (8, "<u4", 1166, "truncated"),  # point_count larger than the data
        (8, "<u4", 1164, "segment counts sum to 1165"),
        (128 + 2 * 7, "<u2", 12, "segment counts sum"),
        (4, "<u4", 0xFFFFFFFF, "truncated"),  # absurd hair_count: sizes checked first
        (12, "<u4", 1, "no points"),
        (12, "<u4", 0x43, "unknown array flags"),
        (328 + 12 * 40 + 4, "<f4", np.nan, "point 40 \\(strand"),
        (328 + 12 * 41, "<f4", np.inf, "point 41"),
    ],
)
def test_hair_inconsistent_bangs(tmp_path, offset, dtype, value, what):
    data = _patch((DATA / "bangs_100.hair").read_bytes(), offset, dtype, value)
    p = broken(tmp_path, "bangs_100.hair", data)
    with raises_for(p, what):
        hio.load_hair(p)


@needs_data
def test_hair_inconsistent_straight(tmp_path):
    data = (DATA / "straight.hair").read_bytes()
    p = broken(tmp_path, "straight.hair", _patch(data, 16, "<u4", 14))  # default segments
    with raises_for(p, "default_segments"):
        hio.load_hair(p)
    p = broken(tmp_path, "straight.hair", _patch(data, 20, "<f4", -0.1))  # default thickness
    with raises_for(p, "default thickness"):
        hio.load_hair(p)
    p = broken(tmp_path, "straight.hair", data + b"\0\0\0\0")
    with raises_for(p, "unexpected bytes"):
        hio.load_hair(p)


def test_hair_thickness_checks(tmp_path):
    a = hio.Strands(np.arange(12.0).reshape(4, 3), np.array([1, 2, 3, 4.0]), np.array([0, 2, 4]), "linear")
    p = tmp_path / "t.hair"
    hio.save_hair(p, a)
    s = hio.load_hair(p, basis="linear")
    np.testing.assert_array_equal(s.radii, a.radii)  # written as diameters, read back halved
    data = p.read_bytes()
    th0 = 128 + 4 + 48
    p2 = broken(tmp_path, p, _patch(data, th0 + 8, "<f4", -2.0))
    with raises_for(p2, "thickness at point 2 \\(strand 1\\)"):
        hio.load_hair(p2)
    p3 = broken(tmp_path, p, _patch(data, th0, "<f4", np.nan), "nan_t.hair")
    with raises_for(p3, "thickness at point 0"):
        hio.load_hair(p3)
    # strand 0: 0 segments -> 1 point (strand 1 takes 2 segments so the sum still fits)
    p4 = broken(tmp_path, p, _patch(_patch(data, 128, "<u2", 0), 130, "<u2", 2), "one_point.hair")
    with raises_for(p4, "strand 0 has 1 vertices"):
        hio.load_hair(p4)
    p5 = broken(tmp_path, p, data, "short.hair")
    with raises_for(p5, "strand 0 has 2 vertices.*bspline"):
        hio.load_hair(p5, basis="bspline")


def test_hair_empty_file(tmp_path):
    p = tmp_path / "empty.hair"
    p.write_bytes(b"")
    with raises_for(p, "short header"):
        hio.load(p)


# --------------------------------------------------------------------------- #
# broken PLY files
# --------------------------------------------------------------------------- #


@needs_data
@pytest.mark.parametrize("cut", [0, 2, 10, 100, 343, 344, 345, 20000, 38264, 38300, 57887])
def test_ply_truncated(tmp_path, cut):
    # curly_100.ply: header 0..343, vertices 344..38263, strands ..38463, edges ..57887
    data = (DATA / "curly_100.ply").read_bytes()
    p = broken(tmp_path, "curly_100.ply", data[:cut])
    with raises_for(p):
        hio.load_ply(p)


@needs_data
@pytest.mark.parametrize(
    "old, new, what",
    [
        (b"ply\n", b"plx\n", "first line"),
        (b"binary_little_endian 1.0", b"binary_middle_endian 1.0", "line 2"),
        (b"binary_little_endian 1.0", b"binary_little_endian 2.0", "line 2"),
        (b"property float x", b"property quad x", "line 5"),
        (b"property float y", b"propertyy float y", "unknown keyword"),
        (b"element vertex 2528", b"element vertex 25x8", "element NAME COUNT"),
        (b"element vertex 2528", b"element vertex 2529", "truncated|strand counts"),
        (b"element vertex 2528", b"element vertex 2527", "strand counts|unexpected"),
        (b"element edge 2428", b"element edge 2429", "truncated"),
        (b"end_header", b"end_headxr", "end_header"),
        (b"property ushort nsegs", b"property ushort nsegs\nproperty ushort nsegs", "twice"),
        (b"format binary_little_endian 1.0\n", b"", "no 'format'"),
        (b"property float z", b"property float w", "'z'"),
        (b"property int vertex1", b"property list int vertex1", "line"),
    ],
)
def test_ply_bad_header(tmp_path, old, new, what):
    data = (DATA / "curly_100.ply").read_bytes()
    assert old in data
    p = broken(tmp_path, "curly_100.ply", data.replace(old, new, 1))
    with raises_for(p, what):
        hio.load_ply(p)


@needs_data
def test_ply_inconsistent(tmp_path):
    data = (DATA / "curly_100.ply").read_bytes()
    h = data.index(b"end_header\n") + 11
    strands = h + 2528 * 15
    edges = strands + 200
    p = broken(tmp_path, "curly_100.ply", _patch(data, strands + 2 * 5, "<u2", 21))
    with raises_for(p, "sum to 2529"):
        hio.load_ply(p)
    p = broken(tmp_path, "curly_100.ply", _patch(data, edges + 8 * 3 + 4, "<i4", 99))
    with raises_for(p, "edge element disagrees"):
        hio.load_ply(p)
    p = broken(tmp_path, "curly_100.ply", _patch(data, h + 15 * 17 + 4, "<f4", np.nan))
    with raises_for(p, "point 17 \\(strand 1\\)"):
        hio.load_ply(p)
    p = broken(tmp_path, "curly_100.ply", data + b"\0")
    with raises_for(p, "unexpected bytes"):
        hio.load_ply(p)


def test_ply_edge_only_rejects(tmp_path):
    xyz = np.arange(18, dtype=np.float64).reshape(6, 3)
    cases = [
        ([[0, 1], [1, 2], [2, 0], [3, 4], [4, 5]], "closed loop"),
        ([[0, 1], [0, 2], [3, 4], [4, 5]], "vertex 0 starts 2"),
        ([[0, 1], [1, 2], [3, 4]], "vertex 5 is on no edge"),
        ([[0, 1], [1, 2], [3, 4], [4, 9]], "outside"),
    ]
    for k, (edges, what) in enumerate(cases):
        p = write_ply(tmp_path / f"edges{k}.ply", "binary_little_endian", xyz, edges=np.array(edges))
        with raises_for(p, what):
            hio.load_ply(p)


def test_ply_ascii_garbage(tmp_path):
    xyz = np.arange(12, dtype=np.float64).reshape(4, 3)
    p = write_ply(tmp_path / "a.ply", "ascii", xyz, nsegs=[1, 1])
    good = p.read_text()
    s = hio.load_ply(p, basis="linear")
    assert s.n_strands == 2
    lines = good.splitlines()
    first = lines.index("end_header") + 2  # 1-based line of the first vertex row
    bad = lines.copy()
    bad[first] = "3.0 4.0 fiv"
    p.write_text("\n".join(bad) + "\n")
    with raises_for(p, f"line {first + 1}: unparsable number 'fiv'"):
        hio.load_ply(p)
    p.write_text(good.replace("\n1\n1\n", "\n1\n1.5\n"))
    with raises_for(p, "not a valid"):
        hio.load_ply(p)
    p.write_text(good + "7 7\n")
    with raises_for(p, "unexpected values"):
        hio.load_ply(p)
    p.write_text(good.rsplit("\n", 3)[0] + "\n")
    with raises_for(p, "truncated"):
        hio.load_ply(p)


# --------------------------------------------------------------------------- #
# Strands validation
# --------------------------------------------------------------------------- #


def test_strands_validation():
    z = np.zeros((4, 3))
    r = np.ones(4)
    S = hio.Strands
    S(z, r, [0, 4], "bezier")
    S(z, r, [0, 4], "bspline")
    for args, what in [
        ((z, r, [0, 4], "hermite"), "basis"),
        ((z[:, :2], r, [0, 4], "linear"), "shape"),
        ((z, r[:3], [0, 4], "linear"), "radii"),
        ((z, r, [0, 3], "linear"), "offsets\\[-1\\]"),
        ((z, r, [1, 4], "linear"), "offsets\\[0\\]"),
        ((z, r, [0, 3, 2, 4], "linear"), "decrease at row 2"),
        ((z, r, [0.0, 4.0], "linear"), "integers"),
        ((z, r, [0, 1, 4], "linear"), "strand 0 has 1"),
        ((z, r, [0, 2, 4], "bspline"), "strand 0 has 2"),
        ((np.zeros((5, 3)), np.ones(5), [0, 5], "bezier"), "3k\\+1"),
        ((z, np.array([1, 1, -1, 1.0]), [0, 2, 4], "linear"), "point 2 \\(strand 1\\)"),
        ((z + [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, np.nan, 0]], r, [0, 2, 4], "linear"), "point 3 \\(strand 1\\)"),
    ]:
        with pytest.raises(ValueError, match=what):
            S(*args, source="src")
    s = S(z, r, [0, 2, 4], "linear")
    assert (s.n_strands, s.n_points, s.n_segments) == (2, 4, 2)
    assert S(np.zeros((0, 3)), np.zeros(0), [0], "linear").n_strands == 0


# --------------------------------------------------------------------------- #
# generators
# --------------------------------------------------------------------------- #


def test_generate_head():
    a = hio.generate_head(2000, 12, seed=5)
    b = hio.generate_head(2000, 12, seed=5)
    c = hio.generate_head(2000, 12, seed=6)
    for k in ("points", "radii", "offsets"):
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k))
    assert not np.array_equal(a.points, c.points)
    assert a.basis == "bspline" and a.n_strands == 2000 and a.n_segments == 2000 * 12
    assert np.all(a.counts == 15)
    pts = a.points.reshape(2000, 15, 3)
    rad = a.radii.reshape(2000, 15)
    # The curve starts at the root on the head (phantom point reflected about it).
    root = (pts[:, 0] + 4 * pts[:, 1] + pts[:, 2]) / 6
    np.testing.assert_allclose(np.linalg.norm(root, axis=1), 10.0, rtol=1e-9)
    # Tapered: thick at the root, ~0 at the tip; never negative.
    assert np.all(rad[:, 1] > 0.03) and np.all(rad[:, -2:] < 1e-3 + rad[:, 1:2] / 10)
    tip_r = (rad[:, -3] + 4 * rad[:, -2] + rad[:, -1]) / 6
    assert np.all(tip_r < 0.01)
    # No strand curve dips into the head (sampled on the B-spline; phantom ends may).
    u = np.linspace(0, 1, 9)
    basis = np.stack([(1 - u) ** 3, 3 * u**3 - 6 * u**2 + 4, -3 * u**3 + 3 * u**2 + 3 * u + 1, u**3], 1) / 6
    win = np.stack([pts[:, i : i + 12] for i in range(4)], axis=2)  # (S, 12 segments, 4, 3)
    curve = np.einsum("uj,sijk->siuk", basis, win)
    assert np.linalg.norm(curve, axis=3).min() >= 10.0 - 1e-9
    # Straight hair when curl=0, catmull-rom and linear bases available.
    s = hio.generate_head(100, 8, curl=0.0, basis="catmull_rom")
    assert s.basis == "catmull_rom" and np.all(s.counts == 9)


def test_generate_furball():
    f = hio.generate_furball()
    assert f.n_segments >= 100_000
    g = hio.generate_furball(500, 4, seed=1)
    h = hio.generate_furball(500, 4, seed=1)
    np.testing.assert_array_equal(g.points, h.points)
    assert g.n_strands == 500 and g.n_segments == 2000
    pts = g.points.reshape(500, 7, 3)
    root = (pts[:, 0] + 4 * pts[:, 1] + pts[:, 2]) / 6
    np.testing.assert_allclose(np.linalg.norm(root, axis=1), 1.0, rtol=1e-9)
    r = np.linalg.norm(pts[:, 1:-1], axis=2)
    assert r.max() < 1.5 and r.min() >= 1.0 - 1e-9
